# plucker_matching: 2D line segments of a posed model matched across views into line tracks — epipolar
# candidates, third-view support, track building and consolidation (match_model_lines.h is the entry).
plucker_add_plugin(matching LINK plucker_core plucker_colmap plucker_model Eigen3::Eigen)
