# Sources of core/distortion.
