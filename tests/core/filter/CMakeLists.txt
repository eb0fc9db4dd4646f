# Tests of core/filter (label core).
