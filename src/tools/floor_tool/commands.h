// floor_tool's sub-commands register themselves here; main.cpp dispatches by name.
#pragma once

#include "../common/command_line.h"

#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
using tool_common::Command;
using tool_common::registerCommand;

}  // namespace tool
}  // namespace floor_features
