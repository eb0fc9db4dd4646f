# Sources of core/egocentric.
