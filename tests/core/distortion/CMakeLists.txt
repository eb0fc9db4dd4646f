# Tests of core/distortion (label core).
