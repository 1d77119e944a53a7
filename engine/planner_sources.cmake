# Sources of the planner part of fleetbed::engine.
