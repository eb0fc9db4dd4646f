# Tests of core/ik (label core).
