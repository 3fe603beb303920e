// GPU time of a span of commands: a GL_TIME_ELAPSED query, through the core
// entry points on GL3 (ARB_timer_query is core in 3.3) and EXT_disjoint_timer_query
// on ES. Without the feature (caps.ext.EXT_disjoint_timer_query false) it times
// nothing and end() reports -1.
#pragma once

#include "platform/device_caps.h"
#include "platform/gl.h"
#include "runtime/gfx/feature_level.h"

namespace glim::gfx {

class GpuTimer {
 public:
  GpuTimer() = default;
  GpuTimer(FeatureLevel level, const platform::DeviceCaps& caps);
  ~GpuTimer();
  GpuTimer(GpuTimer&& other) noexcept;
  GpuTimer& operator=(GpuTimer&& other) noexcept;
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  bool available() const { return query_ != 0; }
  void begin();
  // Waits for the result: milliseconds, or -1 without a timer.
  double end();

 private:
  void release();
  FeatureLevel level_ = FeatureLevel::Gles2;
  GLuint query_ = 0;
};

}  // namespace glim::gfx
