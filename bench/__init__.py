"""Benchmarks (``minidiarc bench``): every figure with a baseline measured in the same run.

One module per benchmark family (:mod:`.ops`, :mod:`.store_scale`, :mod:`.bus_rtt`,
:mod:`.simulation`, :mod:`.understanding`, :mod:`.dialogue`, :mod:`.startup`, :mod:`.reaction`), each
declaring the figures it produces (:class:`~minidiarc.bench.figures.Spec`, with the issue's target) and a
``measure(ctx)`` that returns measurements by figure name. :mod:`.runner` runs the families in an
explicit order and turns what each measured into :class:`~minidiarc.bench.figures.Figure` values; a
figure a family could not measure (its parts do not exist yet, or it failed) is still reported, as
"not available" with the reason — never a made-up number. :mod:`.report` renders the table or the
JSON object; :mod:`.command` is the command-line face. Nothing here is a timed unit test: the figures
are reported, not asserted.
"""
