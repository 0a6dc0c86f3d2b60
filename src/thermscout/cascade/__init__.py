"""Viola-Jones Haar cascades for thermal images: trainer, OpenCV XML, shipped detectors.

``train_cascade`` trains; ``write_cascade``/``read_cascade`` speak OpenCV's XML (loadable by
``cv2.CascadeClassifier``); ``PersonVerifier`` verifies detector candidates (``PersonScorer`` scores them) and
``locate_head``/``locate_hands``/``PartLocator`` find body parts for heartbeat ROIs.
"""

from thermscout.cascade.data import augment, to_gray8
from thermscout.cascade.detect import (
    MODELS_DIR,
    PartLocator,
    PersonScorer,
    PersonVerifier,
    detect,
    load_model,
    locate_hands,
    locate_head,
    model_path,
    scan,
    verify_people,
)
from thermscout.cascade.errors import CascadeError
from thermscout.cascade.features import HaarFeatures, haar_features, integral
from thermscout.cascade.model import Cascade, Stage
from thermscout.cascade.train import NegativeImage, NegativeSampler, TrainResult, train_cascade
from thermscout.cascade.xml import read_cascade, write_cascade

__all__ = [
    "MODELS_DIR",
    "Cascade",
    "CascadeError",
    "HaarFeatures",
    "NegativeImage",
    "NegativeSampler",
    "PartLocator",
    "PersonScorer",
    "PersonVerifier",
    "Stage",
    "TrainResult",
    "augment",
    "detect",
    "haar_features",
    "integral",
    "load_model",
    "locate_hands",
    "locate_head",
    "model_path",
    "read_cascade",
    "scan",
    "to_gray8",
    "train_cascade",
    "verify_people",
    "write_cascade",
]
