"""From the model to numbers: trim, linearization, modes, grids of points and the stability of a point."""
