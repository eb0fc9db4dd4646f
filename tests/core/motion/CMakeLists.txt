# Tests of core/motion (label core).
