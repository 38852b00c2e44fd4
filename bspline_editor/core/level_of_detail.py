"""Placeholder."""
import numpy as np

def counts_for_lengths(length_px, px_per_segment=3.0, most=256):
    length_px = np.nan_to_num(np.asarray(length_px, float), nan=0.0, posinf=most * px_per_segment)
    return np.clip(np.ceil(np.minimum(length_px, most*px_per_segment) / px_per_segment).astype(np.int64) + 1, 2, most)
