// Everything a 2D disk contact law is built from (installed with gouge, for
// laws in and out of the tree). The parts, one header each in gouge/contact/:
//   columns.hpp    the contact columns every law provides (names, units,
//                  meaning; kn and ks are tangent stiffnesses), the history
//                  a contact forgets when it opens
//   geometry.hpp   disk-disk and disk-flat-wall geometry, YADE's relative
//                  velocity, the shear-force rotation, forces and torques
//   lifecycle.hpp  the start (touch, begin_contact) and end (store) of a
//                  contact's step
//   blocks.hpp     the loop over contacts in fixed blocks with per-block
//                  energy sums (the same bits for any thread count)
//   reduction.hpp  the per-particle force reduction in a fixed order
//   energy.hpp     the law's energy account (dissipation, onset work, its
//                  own elastic energy, flat walls' work)
//   timestep.hpp   the critical timestep from the tangent stiffnesses
//   stiffness.hpp  the linear stiffness rule of the built-in laws
//   stiffness_view.hpp  the contacts' kn and ks for the engines that read
//                  them: per-contact columns, or one uniform pair of values
// A scalar law to copy: plugins/rate_state/rate_state.cpp (in the tree) or
// docs/examples/hertz_mindlin/hertz_mindlin.cpp (out of the tree).
#pragma once

#include "gouge/contact/blocks.hpp"
#include "gouge/contact/columns.hpp"
#include "gouge/contact/energy.hpp"
#include "gouge/contact/geometry.hpp"
#include "gouge/contact/lifecycle.hpp"
#include "gouge/contact/reduction.hpp"
#include "gouge/contact/stiffness.hpp"
#include "gouge/contact/stiffness_view.hpp"
#include "gouge/contact/timestep.hpp"
