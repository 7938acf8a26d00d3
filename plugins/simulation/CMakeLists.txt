# plucker_simulation: simulated COLMAP models (lib/plucker/sim's scenes with cameras, tracks and
# observations), their perturbation, and simulated line detections with noise, misses and clutter.
plucker_add_plugin(simulation LINK plucker_core plucker_colmap Eigen3::Eigen)
