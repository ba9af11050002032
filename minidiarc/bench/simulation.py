from .runner import Family
FAMILY = Family("simulation", "simulation", (), lambda ctx: {})
