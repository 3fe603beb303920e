// glim-info: makes a headless context and prints its DeviceCaps and which
// provider made it. Exit codes: 0 ok, 1 usage error, 2 no context.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <string>

#include "platform/context.h"
#include "platform/device_caps.h"

namespace {

const char* kUsage =
    "usage: glim-info [--api gles2|gl3] [--json] [--provider NAME[,NAME...]] [--debug]\n"
    "  --api       the API to ask for (default gles2)\n"
    "  --json      print JSON instead of text\n"
    "  --provider  try only these providers, comma-separated, in this order:\n"
    "              egl-surfaceless, egl-device, egl, osmesa (default: all, in that order)\n"
    "  --debug     ask for a debug context and print the driver's messages\n";

int usageError(const std::string& message) {
  std::fprintf(stderr, "glim-info: %s\n%s", message.c_str(), kUsage);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glim::platform;
  Api api = Api::GLES2;
  bool json = false;
  ContextOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--debug") {
      options.debug = true;
    } else if (arg == "--api") {
      if (!hasValue) return usageError("--api needs a value");
      if (!parseApi(argv[++i], &api)) return usageError(std::string("unknown API: ") + argv[i]);
    } else if (arg == "--provider") {
      if (!hasValue) return usageError("--provider needs a value");
      options.order.clear();
      const std::string list = argv[++i];
      for (size_t start = 0; start <= list.size();) {
        size_t end = list.find(',', start);
        if (end == std::string::npos) end = list.size();
        Provider provider;
        if (!parseProvider(list.substr(start, end - start), &provider))
          return usageError("unknown provider: " + list.substr(start, end - start));
        options.order.push_back(provider);
        start = end + 1;
      }
    } else {
      return usageError("unknown argument: " + arg);
    }
  }

  auto context = createHeadlessContext(api, options);
  if (!context) {
    std::fprintf(stderr, "glim-info: %s\n", context.message().c_str());
    return 2;
  }
  const DeviceCaps caps = queryDeviceCaps();
  if (json) {
    nlohmann::ordered_json out;
    out["provider"] = context.value()->providerName();
    out["platform"] = context.value()->platformInfo();
    out["caps"] = nlohmann::ordered_json::parse(toJson(caps));
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%-32s %s\n%-32s %s\n%s", "provider", context.value()->providerName(), "platform",
                context.value()->platformInfo().c_str(), toText(caps).c_str());
  }
  return 0;
}
