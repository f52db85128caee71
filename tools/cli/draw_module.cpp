// libdynobs_draw.so: the drawing use cases (dynobs_app_view) behind one C entry point, loaded by
// the dynobs executable only when a command draws (app/draw.hpp).
#include "dynobs/app/draw.hpp"
#include "dynobs/app/video.hpp"
#include "dynobs/app/view.hpp"

extern "C" __attribute__((visibility("default"))) const dynobs::app::DrawModule*
dynobs_draw_module() {
  static const dynobs::app::DrawModule module{dynobs::app::kDrawModuleAbi,
                                              &dynobs::app::run_with_video, &dynobs::app::view_run};
  return &module;
}
