"""The seed's aircraft model (000, eqs. (1)-(80)): ISA atmosphere, aircraft data, aerodynamics, thrust, dynamics.

Also the real limits of each aircraft (M_MO, V_MO, +2.5 g) beside the model's own.
"""
