# Sources of the run_files part of fleetbed::engine.
