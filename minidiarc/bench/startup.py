from .runner import Family
FAMILY = Family("startup", "startup", (), lambda ctx: {})
