// Internal to platform/: the provider back ends createHeadlessContext tries.
// Each returns a native context that is current on the calling thread, or an
// error saying why this provider cannot make one (without the provider name,
// which the caller prefixes).
#pragma once

#include <memory>

#include "platform/context.h"

namespace glim::platform::detail {

Result<std::unique_ptr<HeadlessContext>> createEglContext(Provider provider, Api api,
                                                          const ContextOptions& options);
Result<std::unique_ptr<HeadlessContext>> createOsMesaContext(Api api,
                                                             const ContextOptions& options);

}  // namespace glim::platform::detail
