# plucker_evaluation: a line map judged against a reference — alignment, correspondence, line
# association and coverage, the orthogonal and quasi-Riemannian comparisons, track scoring against
# labelled segments — and its JSON document (evaluation_json.h, the one `evaluate --json` writes).
# nlohmann_json (header only) and the version header are used by evaluation_json.cc alone.
find_package(nlohmann_json 3 REQUIRED)
plucker_add_plugin(evaluation LINK plucker_core plucker_colmap plucker_model Eigen3::Eigen)
target_link_libraries(plucker_evaluation PRIVATE $<BUILD_INTERFACE:plucker_version>
                                                 $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
