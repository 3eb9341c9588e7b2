#pragma once
// The march settings a 3D test scene hands on, alike for the volume and the dome: to the view
// the OpenCL renderer takes, and to the double reference (tests/reference/march_reference.hpp).
// The scenes differ in their defaults and cameras only, so these are templates over the scene.
#include "sim_side/color/colormap.hpp"
#include "tests/reference/march_reference.hpp"

namespace helio::test {

template <class View, class Scene>
void set_march_view(View& v, const Scene& sc) {
  v.region = sc.region();
  v.domain = sc.domain();
  v.samples = sc.samples;
  v.step_size = sc.step_size;
  v.early_term_alpha = sc.early_term_alpha;
  v.preintegrate = sc.preintegrate;
}

// Everything but `log` (the dome scene is always linear) and the reference's own fields.
template <class Scene>
void set_march_reference(reference::MarchRefScene& rs, const Scene& sc) {
  rs.values = sc.field.values;
  rs.cells = sc.field.box.n;
  rs.domain = sc.domain();
  rs.region = sc.region();
  rs.samples = sc.samples;
  rs.step_size = sc.step_size;
  rs.early_term_alpha = sc.early_term_alpha;
  rs.preintegrate = sc.preintegrate;
  rs.colormap = find_colormap(sc.colormap);
  rs.ramp = sc.ramp;
  rs.min = sc.min;
  rs.max = sc.max;
  rs.background = sc.background;
}

}  // namespace helio::test
