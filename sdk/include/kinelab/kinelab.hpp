#pragma once
/// \file
/// Everything a plugin needs: include this one header.
#include "kinelab/abi.hpp"
#include "kinelab/data.hpp"
#include "kinelab/data/body_model.hpp"
#include "kinelab/description.hpp"
#include "kinelab/error.hpp"
#include "kinelab/number_text.hpp"
#include "kinelab/params.hpp"
#include "kinelab/plugin.hpp"
#include "kinelab/suggest.hpp"
#include "kinelab/value.hpp"
