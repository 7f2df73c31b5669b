"""Time responses: one trajectory (non-linear or linear), batched RK4 trajectories and the Monte-Carlo wind shear."""
