from .runner import Family
FAMILY = Family("bus_rtt", "bus_rtt", (), lambda ctx: {})
