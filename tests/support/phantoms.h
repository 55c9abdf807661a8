#pragma once
// The engine's phantoms under the names the tests have always used.
#include "tfs/core/phantoms.h"

namespace tfs::test {

using phantom::headLike;
using phantom::nestedShellCore;
using phantom::shell;
using phantom::slabs;
using phantom::sphere;
using phantom::sphereRows;
using phantom::twoMaterial;

}  // namespace tfs::test
