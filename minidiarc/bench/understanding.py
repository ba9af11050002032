from .runner import Family
FAMILY = Family("understanding", "understanding", (), lambda ctx: {})
