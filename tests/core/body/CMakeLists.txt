# Tests of core/body (label core).
