# plucker_colmap: COLMAP sparse models (cameras, images, points3D in text and binary) plus plucker's
# line files (lines2D.txt, lines3D.txt), and the model-level pipeline. Eigen, the standard library and
# plucker_core only.
plucker_add_plugin(colmap LINK plucker_core Eigen3::Eigen)
