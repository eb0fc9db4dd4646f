# Tests of core/calibration (label core).
