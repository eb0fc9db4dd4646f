# Sources of core/motion.
