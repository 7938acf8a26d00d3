"""plucker: 3D line and point triangulation, refinement and line-map metrics for COLMAP models.

The Python face of plucker's C++ library (Wu et al. 2015, *Algebraic Error Based Triangulation and
Metric of Lines*; Kanatani et al. 2010, *Optimization without Search*). Everything numerical runs in
C++; arrays go in and out as numpy float64 (float32, integer and other array-likes of real numbers are
converted on the way in; complex arrays are refused with a TypeError).

Conventions (the same as the C++ library and the CLI):
  * Plücker order L = (m; d): moment first, then direction (m = x × y, d = y − x for points x, y);
    unit norm, sign free; every comparison is sign invariant.
  * Cameras: 3×4 projection matrices P (x ∝ P·X), any scale and sign. Poses (COLMAP): cam_from_world,
    X_cam = R·X_world + t, quaternions (w, x, y, z).
  * Pixels: origin at the upper-left image corner, first pixel centre at (0.5, 0.5).
  * Angles in radians (d_qr, d_orth, line_angle) except where a name says _deg.

Errors: ValueError for malformed arguments (shapes, names, NaN/Inf), ModelError for models that cannot
be read, written or used (the message names the file and line, or the element). A track that cannot be
triangulated is not an error: its result has a status and a message.
"""

from ._ext import (
    __version__,
    # lines
    PluckerLine,
    LineTriangulation,
    LineBatch,
    triangulate_line,
    triangulate_lines,
    line_methods,
    paper_line_tracks,
    # points
    PointTriangulation,
    PointBatch,
    triangulate_point,
    triangulate_points,
    point_methods,
    # metrics
    d_qr,
    d_orth,
    d_euclid,
    line_angle,
    line_distance,
    # models
    ModelError,
    Reconstruction,
    Camera,
    Rigid3d,
    Image,
    Point2D,
    Points2D,
    Point3D,
    Track,
    TrackElement,
    LineSegment2D,
    Line3D,
    LineTrack,
    LineTrackElement,
    camera_model_names,
    read_image_maps,
    INVALID_POINT3D_ID,
    INVALID_LINE3D_ID,
    # pipeline
    triangulate,
    TriangulationReport,
    refine,
    BundleAdjustmentOptions,
    BundleAdjustmentSummary,
    IntrinsicsConstraintReport,
    CameraIntrinsicsConstraint,
    IntrinsicParameterConstraint,
    evaluate,
    ModelAlignment,
    align_models,
    simulate,
    line_track_views,
    point_track_views,
    # line matching and other tools' line maps
    LineMatchingOptions,
    LineMatchingResult,
    match_lines,
    export_line_map,
    import_line_map,
)
from ._pycolmap import from_pycolmap, to_pycolmap

try:  # line detection: only when plucker was built with plugins/opencv (OpenCV with contrib)
    from ._ext import ImageDetectionReport, LineDetectionResult, detect_lines, line_detectors
except ImportError:  # pragma: no cover
    pass

try:  # line mapping: only when plucker was built with OpenCV with contrib (plugins/opencv)
    from ._ext import LineMapResult, map_lines
except ImportError:  # pragma: no cover
    pass

__all__ = [name for name in dir() if not name.startswith("_")] + ["__version__"]
