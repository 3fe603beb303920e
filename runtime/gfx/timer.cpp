#include "runtime/gfx/timer.h"

#include <utility>

namespace glim::gfx {

GpuTimer::GpuTimer(FeatureLevel level, const platform::DeviceCaps& caps) : level_(level) {
  if (!caps.ext.EXT_disjoint_timer_query) return;
  if (level == FeatureLevel::Gl3)
    glGenQueries(1, &query_);
  else
    glGenQueriesEXT(1, &query_);
}

GpuTimer::~GpuTimer() { release(); }

void GpuTimer::release() {
  if (!query_) return;
  if (level_ == FeatureLevel::Gl3)
    glDeleteQueries(1, &query_);
  else
    glDeleteQueriesEXT(1, &query_);
  query_ = 0;
}

GpuTimer::GpuTimer(GpuTimer&& other) noexcept : level_(other.level_), query_(std::exchange(other.query_, 0u)) {}

GpuTimer& GpuTimer::operator=(GpuTimer&& other) noexcept {
  if (this != &other) {
    release();
    level_ = other.level_;
    query_ = std::exchange(other.query_, 0u);
  }
  return *this;
}

void GpuTimer::begin() {
  if (!query_) return;
  if (level_ == FeatureLevel::Gl3)
    glBeginQuery(GL_TIME_ELAPSED, query_);
  else
    glBeginQueryEXT(GL_TIME_ELAPSED_EXT, query_);
}

double GpuTimer::end() {
  if (!query_) return -1.0;
  GLuint64 ns = 0;
  if (level_ == FeatureLevel::Gl3) {
    glEndQuery(GL_TIME_ELAPSED);
    glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
  } else {
    glEndQueryEXT(GL_TIME_ELAPSED_EXT);
    glGetQueryObjectui64vEXT(query_, GL_QUERY_RESULT, &ns);
  }
  return double(ns) * 1e-6;
}

}  // namespace glim::gfx
