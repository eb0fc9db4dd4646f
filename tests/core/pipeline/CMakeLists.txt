# Tests of core/pipeline (label core).
