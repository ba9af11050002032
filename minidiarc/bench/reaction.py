from .runner import Family
FAMILY = Family("reaction", "reaction", (), lambda ctx: {})
