#include "plucker/steps/evaluate.h"

#include <string>
#include <tuple>

#include "plucker/evaluation/geometric_line_evaluation.h"

namespace plucker {
namespace steps {

Status Evaluate(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                const evaluation::EvaluationOptions& options_in, EvaluateReport* report) {
  *report = EvaluateReport();
  if (Status status = evaluation::CheckEvaluationInputs(reference, estimate); !status.ok()) {
    const bool reference_side = status.message().rfind("reference: ", 0) == 0;
    report->refused = reference_side ? EvaluateReport::Refused::kReference : EvaluateReport::Refused::kEstimate;
    return status;
  }
  evaluation::EvaluationOptions options = options_in;
  if (options.matching == evaluation::LineMatching::kAuto) {
    options.matching = evaluation::LineIdsShared(reference, estimate) ? evaluation::LineMatching::kIds
                                                                      : evaluation::LineMatching::kGeometric;
  }
  if (options.matching == evaluation::LineMatching::kGeometric) {
    for (const auto& [model, side, refused] : {std::tuple{&reference, "reference", EvaluateReport::Refused::kReference},
                                               std::tuple{&estimate, "estimate", EvaluateReport::Refused::kEstimate}}) {
      if (model->lines3D.empty()) {
        report->refused = refused;
        return Status::Error(
            std::string("the ") + side +
            " has no 3D lines (no rows in lines3D.txt, or no such file): nothing to match by geometry");
      }
    }
  }
  std::string error;
  if (!evaluation::EvaluateModel(reference, estimate, options, &report->evaluation, &error)) {
    report->refused = EvaluateReport::Refused::kComparison;
    return Status::Error(error);
  }
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
