from .runner import Family
FAMILY = Family("dialogue", "dialogue", (), lambda ctx: {})
