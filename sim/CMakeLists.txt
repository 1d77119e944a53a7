# fleetbed::sim — Box2D world, car bodies, contact recording, runner, batch runner.
