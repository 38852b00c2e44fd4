"""Benchmarks of bspline-editor (not timed tests; CI does not run them).

``python -m bspline_editor.bench [--json] [--quick]`` runs the core benchmark
(:mod:`.core`: the span sampler and ``Curve.evaluate`` against scipy);
``python -m bspline_editor.bench --drag [--json]`` the drag benchmark of the
window (:mod:`.drag`, imported only then, so the core benchmark never loads Qt).
"""
