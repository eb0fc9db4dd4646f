# Sources of core/ik.
