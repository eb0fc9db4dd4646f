# Sources of core/pipeline.
