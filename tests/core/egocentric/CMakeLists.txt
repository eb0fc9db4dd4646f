# Tests of core/egocentric (label core).
