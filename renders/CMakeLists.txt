# fleetbed::renders — OSMesa context, scene drawing, PNG/video writers, plots.
