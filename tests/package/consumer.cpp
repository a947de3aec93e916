#include <ezskiros/onto/skiros.hpp>

static_assert(std::derived_from<cora::Robot, sumo::Device>);

int main() {
  return ezs_gen_skiros::set::class_count > 0 ? 0 : 1;
}
