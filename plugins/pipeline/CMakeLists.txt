# plucker_pipeline: plucker's model-level steps on a COLMAP model — the bridge from model to core views,
# point and line triangulation of a whole model, evaluation against a reference, simulated scenes.
# Eigen, the standard library, plucker_core and plucker_colmap only.
plucker_add_plugin(pipeline LINK plucker_core plucker_colmap Eigen3::Eigen)
