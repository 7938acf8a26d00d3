# plucker_model: a COLMAP model as the core sees it — its views (model_views: cameras and observed
# segments for lib/'s triangulators) and the model-level steps on all its tracks: point and line
# triangulation (in parallel over tracks), line outlier removal and the members unlike their track's
# descriptors (unlike_segments). Eigen, plucker_core and plucker_colmap.
plucker_add_plugin(model LINK plucker_core plucker_colmap Eigen3::Eigen)
