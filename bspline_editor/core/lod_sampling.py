"""The old home of the level-of-detail sampler: :class:`LodSampler` is now the one sampler of
:mod:`.sampling`, and the planning of counts lives in :mod:`.level_of_detail`. Kept so that
``from bspline_editor.core.lod_sampling import LodSampler, counts_for_lengths`` still works."""

from .level_of_detail import counts_for_lengths
from .sampling import LodSampler

__all__ = ["LodSampler", "counts_for_lengths"]
