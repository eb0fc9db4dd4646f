# Sources of core/calibration.
