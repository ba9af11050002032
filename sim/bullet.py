"""pybullet, imported here with its build banner silenced; the modules of sim/ take it from this module,
so that the package itself (``minidiarc.sim.config``, read by processes that simulate nothing) does not
load it."""

from minidiarc.sim.quiet import silenced_output

with silenced_output():             # the first import of pybullet prints its build banner from C
    import pybullet
    import pybullet_data
    from pybullet_utils.bullet_client import BulletClient

__all__ = ["BulletClient", "pybullet", "pybullet_data"]
