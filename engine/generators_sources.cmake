# Sources of the scenario generators of fleetbed::engine.
