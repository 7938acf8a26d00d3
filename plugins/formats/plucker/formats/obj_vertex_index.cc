#include "plucker/formats/obj_vertex_index.h"

#include <string_view>

namespace plucker {
namespace formats {
namespace internal {

long ObjVertexIndex(const colmap::internal::Fields& fields, size_t i, long vertices_so_far) {
  std::string_view field = fields[i];
  field = field.substr(0, field.find('/'));
  long value = 0;
  bool negative = false;
  size_t k = 0;
  if (!field.empty() && field[0] == '-') negative = true, k = 1;
  if (k == field.size()) fields.Fail("vertex reference '" + std::string(fields[i]) + "' is not an integer");
  for (; k < field.size(); ++k) {
    if (field[k] < '0' || field[k] > '9' || value > 100000000000L) {
      fields.Fail("vertex reference '" + std::string(fields[i]) + "' is not an integer");
    }
    value = 10 * value + (field[k] - '0');
  }
  if (value == 0) fields.Fail("vertex reference 0 (OBJ counts vertices from 1)");
  if (negative) {
    if (value > vertices_so_far) {
      fields.Fail("vertex reference -" + std::to_string(value) + " reaches before the first vertex");
    }
    return vertices_so_far - value;
  }
  return value - 1;
}

}  // namespace internal
}  // namespace formats
}  // namespace plucker
