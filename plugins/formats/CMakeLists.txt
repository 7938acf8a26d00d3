# plucker_formats: line maps in other systems' files — OBJ and PLY polylines, LIMAP's tracks, Line3D++
# and VGG's .l3d — read into and written from a COLMAP model's lines. plucker_colmap only.
plucker_add_plugin(formats LINK plucker_core plucker_colmap Eigen3::Eigen)
