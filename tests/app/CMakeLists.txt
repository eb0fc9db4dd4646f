# Tests of the egoreach-cli commands (label app).
