"""The foundation every layer stands on: constants, errors, range checks, units, files, processes, colours, display.

Nothing here imports another part of flightdyn, so any layer may use it.
"""
