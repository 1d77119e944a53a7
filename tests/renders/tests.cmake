# Tests of the renders area.
