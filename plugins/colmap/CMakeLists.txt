# plucker_colmap: COLMAP sparse models — camera models (sensor/), the scene types (scene/) and their
# files (io/: cameras, images, points3D in text and binary, plucker's lines2D.txt / lines3D.txt,
# image_maps.txt, atomic writes). Eigen, the standard library and plucker_core only.
plucker_add_plugin(colmap LINK plucker_core Eigen3::Eigen)
