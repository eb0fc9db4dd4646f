# Sources of core/body.
