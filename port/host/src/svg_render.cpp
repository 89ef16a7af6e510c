// placeholder
#include "mpso_host/svg.hpp"
namespace mpso_host {
std::string render_svg(const Scenario&, const PlanResult&, const SvgCaption&) { return "<svg/>"; }
}
