# Sources of the tracker part of fleetbed::engine.
