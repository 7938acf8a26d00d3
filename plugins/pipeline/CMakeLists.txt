# plucker_pipeline: plucker's model-level steps on a COLMAP model — the bridge from model to core views,
# point and line triangulation of a whole model, evaluation against a reference, simulated scenes.
# Eigen, the standard library (threads: triangulation runs over tracks in parallel), plucker_core and
# plucker_colmap only.
find_package(Threads REQUIRED)
plucker_add_plugin(pipeline LINK plucker_core plucker_colmap Eigen3::Eigen Threads::Threads)
