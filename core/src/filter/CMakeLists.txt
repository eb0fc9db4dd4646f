# Sources of core/filter.
