// rptdem/rptdem.hpp: everything a host needs, in one include (no Boost: see units/units.hpp).
#pragma once

#include "rptdem/version.hpp"

#include "rptdem/core/bounds.hpp"
#include "rptdem/core/concepts.hpp"
#include "rptdem/core/energy.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/kinematics_builders.hpp"
#include "rptdem/core/kinematics_check.hpp"
#include "rptdem/core/parameter_error.hpp"
#include "rptdem/core/shear_frame.hpp"
#include "rptdem/core/vec.hpp"

#include "rptdem/kinetics/eyring.hpp"
#include "rptdem/kinetics/presets.hpp"
#include "rptdem/kinetics/rate_laws.hpp"
#include "rptdem/kinetics/rpt.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

#include "rptdem/contact/flat_joint.hpp"
#include "rptdem/contact/linear.hpp"
#include "rptdem/contact/material.hpp"

#include "rptdem/hybrid/assignment.hpp"
#include "rptdem/hybrid/hybrid.hpp"
#include "rptdem/hybrid/pair_hash.hpp"
