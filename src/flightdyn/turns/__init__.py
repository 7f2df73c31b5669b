"""Coordinated level turns (seed 001): the exact relations, the pilots' rules, the tables and what an aircraft can do."""
