# Tests of core/retarget (label core).
