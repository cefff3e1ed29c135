"""Chapter 2 imaging, thesis sec. 2.3.2, eqs. (2.29)-(2.32), Table 2.1, Figs. 2.8-2.11.

Submodules (imported explicitly, so that the light ones stay cheap at Snakefile parse time):

- :mod:`camless.imaging.checks` -- cross-field configuration checks (stdlib only)
- :mod:`camless.imaging.planck` -- band radiance (2.29), in-situ Planck function (2.32)
- :mod:`camless.imaging.optics` -- view geometry (Table 2.1), ambient transmissivity
- :mod:`camless.imaging.render` -- synthetic IR frames from the two-zone model, with truth
- :mod:`camless.imaging.segmentation` -- median filter, K-means of (2.30), mixed-zone decision,
  partial-pixel mixture fractions
- :mod:`camless.imaging.thermometry` -- N(theta), normalized intensities, zone temperatures
- :mod:`camless.imaging.eta_calibration` -- eta by the temperature and area routes
- :mod:`camless.imaging.chain` -- the chain on a stack of frames (scripts and tests share it)
- :mod:`camless.imaging.metrics` -- adjusted Rand index
- :mod:`camless.imaging.peers` -- cv2.kmeans and SLIC on the same frames
- :mod:`camless.imaging.byo` -- bring-your-own frames, validated
- :mod:`camless.imaging.params` -- settings from config
"""
