// Eigen keeps one value for the whole process, the cache sizes its matrix
// products are blocked by, in a function-local static that the first product
// sets. The library sets it when it is loaded (Eigen::initParallel, which
// Eigen's documentation asks for before threads call it), so two hosts'
// threads that start their first products at once only read it
// (docs/dependencies.md, "Threads").
#include <Eigen/Core>

namespace seat {
namespace {

struct EigenStatics {
  EigenStatics() { Eigen::initParallel(); }
};
const EigenStatics eigen_statics;

}  // namespace
}  // namespace seat
