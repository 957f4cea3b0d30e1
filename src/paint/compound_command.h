#pragma once
// Several document commands done and undone as one history entry: a painted stroke
// brings the view it was painted from and the tool settings it used, and Ctrl+Z takes
// all of them back together.

#include <memory>
#include <string>
#include <vector>

#include "paint/document.h"

namespace overcoat {

// Applies `parts` in order and reverts them in reverse order. If a part throws on apply,
// the parts already applied are reverted before the error propagates.
std::unique_ptr<DocumentCommand> compoundCommand(std::string name, std::vector<std::unique_ptr<DocumentCommand>> parts);

}  // namespace overcoat
