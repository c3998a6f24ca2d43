#include "app/viewer/lab_questions.hpp"

#include <algorithm>

#include "app/viewer/playback.hpp"

namespace skinlab::viewer {

namespace {

struct QuestionScene {
  const char* id;
  CylinderWeights weights;
  double frame;  // one key a second: frame 2 is key 2, 60°
  bool playing, bind;
  bool skeleton, wireframe, weight_colours, error_view;
  bool on_model = false;  // the cat's (Q24-25): the first listed model that is not the cylinder, when there is one
};

// In the sheet's order. The skinning questions open on the error view: where the
// student's surface leaves the reference's shows at once.
constexpr QuestionScene kScenes[] = {
    {"Q3", CylinderWeights::linear, 0.0, false, true, false, true, false, false},
    {"Q8", CylinderWeights::linear, 0.0, false, true, true, false, false, false},
    {"Q10", CylinderWeights::rigid, 1.0, false, false, true, false, false, false},
    {"Q11", CylinderWeights::rigid, 1.0, false, false, true, false, false, false},
    {"Q13", CylinderWeights::rigid, 0.0, true, false, true, false, false, false},
    {"Q14", CylinderWeights::rigid, 0.0, true, false, true, false, false, false},
    {"Q15", CylinderWeights::rigid, 0.0, true, false, true, false, false, false},
    {"Q16", CylinderWeights::rigid, 1.0, false, false, true, false, true, false},
    {"Q17", CylinderWeights::rigid, 2.0, false, false, false, false, false, true},
    {"Q18", CylinderWeights::rigid, 2.0, false, false, false, false, false, true},
    {"Q19", CylinderWeights::rigid, 2.0, false, false, false, false, false, true},
    {"Q20", CylinderWeights::linear, 2.0, false, false, false, false, true, false},
    {"Q21", CylinderWeights::linear, 1.5, false, false, true, false, false, true},
    {"Q22", CylinderWeights::linear, 1.5, false, false, true, false, false, true},
    {"Q23", CylinderWeights::linear, 0.0, true, false, true, false, false, true},
    {"Q24", CylinderWeights::linear, 0.0, true, false, true, false, false, true, true},
    {"Q25", CylinderWeights::linear, 2.0, false, false, false, false, true, false, true},
    {"Q28", CylinderWeights::linear, 2.0, false, false, false, false, false, false},
};

}  // namespace

bool apply_lab_question(ViewerApp& app, const std::string& id, float aspect) {
  const auto* s =
      std::find_if(std::begin(kScenes), std::end(kScenes), [&](const QuestionScene& q) { return id == q.id; });
  if (s == std::end(kScenes) || !app.lab()) return false;
  app.lab()->selected_question = id;
  // The question's subject: the cylinder, or the cat (a model listed with --lab).
  int subject = -1;
  for (int i = 0; i < app.slot_count() && subject < 0; ++i)
    if (app.slot(i).is_cylinder() != s->on_model) subject = i;
  if (subject >= 0 && subject != app.current()) app.select(subject, aspect);
  CylinderParams params = app.cylinder_params();
  if (params.weights != s->weights) {
    params.weights = s->weights;
    app.rebuild_cylinder(params, aspect);
  }
  ViewSettings& v = app.settings();
  v.bind_pose = s->bind;
  v.display.mesh = true;
  v.display.skeleton = s->skeleton;
  v.display.wireframe = s->wireframe;
  v.display.colouring = s->weight_colours ? gpu::Colouring::weights : gpu::Colouring::shaded;
  v.display.skinning = id == "Q28" ? gpu::Skinning::gpu : v.display.skinning;
  v.lab_error_view = s->error_view;
  v.split_differs = SplitSetting::lab;
  if (!v.split) app.set_split(true, aspect);
  if (Player* p = app.player()) {
    p->seek_frame(std::min(s->frame, last_frame(*p)));
    p->set_playing(s->playing);
  }
  app.update(0.0);
  return true;
}

}  // namespace skinlab::viewer
