"""Handling qualities (MIL-F-8785C), the state feedback on the PHR, its robustness and the PHR limits."""
