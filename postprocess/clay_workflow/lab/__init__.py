"""The virtual lab tests (unconfined compression, direct shear), packing measures and the
calibration; imports only io."""
