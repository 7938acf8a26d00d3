# plucker_ceres: the orthonormal line manifold, templated cost functors (points and lines, COLMAP camera
# models), ML line triangulation and the bundle adjuster. Ceres 2.1 (Debian libceres-dev).
find_package(Ceres 2.1 REQUIRED)
plucker_add_plugin(ceres LINK plucker_core plucker_colmap Ceres::ceres Eigen3::Eigen)
