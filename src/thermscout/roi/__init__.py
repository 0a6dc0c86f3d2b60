"""Body parts and regions of interest for pulse and breathing measurement (paper 000 §III-A/B)."""

from thermscout.roi.extract import (
    BAND_K,
    BAND_UNITS_8BIT,
    NMS_OVERLAP,
    ROI_SIZES_PX,
    Region,
    extract_rois,
    nms,
    overlap_of_smaller,
    square_roi,
    threshold_regions,
)
from thermscout.roi.parts import BodyParts, PartLocator, drop_parts, locate_parts, located_parts

__all__ = [
    "BAND_K", "BAND_UNITS_8BIT", "NMS_OVERLAP", "ROI_SIZES_PX", "BodyParts", "PartLocator",
    "Region", "drop_parts", "extract_rois", "locate_parts", "located_parts", "nms",
    "overlap_of_smaller", "square_roi", "threshold_regions",
]
