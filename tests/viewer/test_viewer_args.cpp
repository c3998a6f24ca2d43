// The viewer's command line: models, the file options that belong to them, and
// the options that set the first view.
#include <catch2/catch.hpp>

#include "app/viewer/viewer_args.hpp"

using namespace skinlab;
using namespace skinlab::viewer;

TEST_CASE("models in order, file options with the MODEL before them", "[args]") {
  const ViewerArgs a = parse_viewer_args({"--mesh", "m0.obj", "dirA", "dirB", "--skeleton", "b.sk", "--texture=t.png"});
  REQUIRE(a.models.size() == 2);
  CHECK(a.models[0].model == "dirA");
  CHECK(a.models[0].mesh == "m0.obj");  // before any MODEL: the first one's
  CHECK(a.models[0].skeleton.empty());
  CHECK(a.models[1].model == "dirB");
  CHECK(a.models[1].skeleton == "b.sk");
  CHECK(a.models[1].texture == "t.png");
  CHECK_THROWS_AS(parse_viewer_args({"--mesh", "m.obj"}), UsageError);  // no MODEL to go with
  CHECK_THROWS_AS(parse_viewer_args({"x", "--mesh", "a", "--mesh", "b"}), UsageError);
}

TEST_CASE("no argument: no model named, defaults everywhere", "[args]") {
  const ViewerArgs a = parse_viewer_args({});
  CHECK(a.models.empty());
  CHECK(a.frames == -1);
  CHECK(a.screenshot.empty());
  CHECK(a.view.show_panel);
  CHECK(a.view.display.mesh);
  CHECK(a.view.display.skinning == gpu::Skinning::gpu);
  CHECK_FALSE(a.print_frames);
  CHECK(parse_viewer_args({"--print-frames"}).print_frames);
  CHECK(a.view.cor_sigma == kDefaultCorSigma);
  CHECK(parse_viewer_args({"--cor-sigma", "0.25"}).view.cor_sigma == 0.25f);
}

TEST_CASE("view options", "[args]") {
  const ViewerArgs a = parse_viewer_args({"cylinder",
                                          "--show",
                                          "skeleton,wireframe,axes",
                                          "--skinning",
                                          "cpu",
                                          "--frames",
                                          "5",
                                          "--screenshot",
                                          "out.png",
                                          "--size",
                                          "640x480",
                                          "--weights",
                                          "smooth",
                                          "--band",
                                          "6",
                                          "--frame",
                                          "2",
                                          "--bind",
                                          "--blink",
                                          "0.75"});
  CHECK_FALSE(a.view.display.mesh);
  CHECK(a.view.display.skeleton);
  CHECK(a.view.display.wireframe);
  CHECK(a.view.display.joint_axes);
  CHECK_FALSE(a.view.display.ground);
  CHECK_FALSE(a.view.show_panel);
  CHECK(a.view.display.skinning == gpu::Skinning::cpu);
  CHECK(a.view.display.method == SkinningMethod::linear_blend);
  CHECK(parse_viewer_args({"--method", "dqs"}).view.display.method == SkinningMethod::dual_quaternion);
  CHECK(a.view.bind_pose);
  CHECK(a.frames == 5);
  CHECK(a.screenshot == "out.png");
  CHECK(a.width == 640);
  CHECK(a.height == 480);
  CHECK(a.frame == Approx(2.0));
  CHECK(a.blink == Approx(0.75f));
  REQUIRE(a.models.size() == 1);
  CHECK(a.models[0].cylinder.weights == CylinderWeights::smooth);
  CHECK(a.models[0].cylinder.band == Approx(6.0f));
  const ViewerArgs h = parse_viewer_args({"--heat", "joint1", "--show", "mesh,weights,bind,panel"});
  CHECK(h.heat_joint == "joint1");
  CHECK(h.view.display.colouring == gpu::Colouring::heatmap);
  CHECK(h.view.display.bind_ghost);
  CHECK(h.view.show_panel);
}

namespace {

// parse_viewer_args's refusal of `args`, or "(accepted)".
std::string message(const std::vector<std::string>& args) {
  try {
    parse_viewer_args(args);
  } catch (const UsageError& e) {
    return std::string(e.what());
  }
  return std::string("(accepted)");
}

}  // namespace

TEST_CASE("bad options are refused with a message naming them", "[args]") {
  CHECK(message({"--frames", "0"}).find("--frames") != std::string::npos);
  CHECK(message({"--frames", "x"}).find("--frames") != std::string::npos);
  CHECK(message({"--size", "640"}).find("--size") != std::string::npos);
  CHECK(message({"--show", "mesh,bones"}).find("bones") != std::string::npos);
  CHECK(message({"--skinning", "tpu"}).find("--skinning") != std::string::npos);
  CHECK(message({"--method", "slerp"}).find("--method") != std::string::npos);
  CHECK(message({"--weights", "soft"}).find("--weights") != std::string::npos);
  CHECK(message({"--frame", "-1"}).find("--frame") != std::string::npos);
  CHECK(message({"--blink", "1.5"}).find("--blink") != std::string::npos);
  CHECK(message({"--cor-sigma", "0"}) == "--cor-sigma expects a number > 0, not '0'");
  CHECK(message({"--cor-sigma", "x"}).find("--cor-sigma") != std::string::npos);
  CHECK_THROWS_WITH(parse_viewer_args({"--cor-sigma", "1e-50"}), "the centres of rotation's sigma must be > 0");
  CHECK(message({"--nope", "1"}).find("--nope") != std::string::npos);
  CHECK(message({"--frames"}).find("needs a value") != std::string::npos);
  CHECK(message({"--frames", "2", "--frames", "3"}).find("twice") != std::string::npos);
}

TEST_CASE("the viewer's command line: --weights and --split-weights", "[weights][args]") {
  ViewerArgs a = parse_viewer_args({"cat", "--weights", "heat"});
  CHECK(a.view.weights == WeightSet{WeightMethod::heat});
  CHECK(a.models[0].cylinder.weights == CylinderParams{}.weights);
  CHECK(a.models[0].weights);  // a mesh without weights of its own takes heat's on load
  CHECK_FALSE(parse_viewer_args({"cylinder", "--weights", "heat"}).models[0].weights);  // it has its own
  CHECK_FALSE(parse_viewer_args({"cat"}).models[0].weights);
  a = parse_viewer_args({"--weights", "rigid", "--band", "3"});  // the cylinder's mode: every model's own
  CHECK(a.view.weights == WeightSet{});
  CHECK(a.cylinder.weights == CylinderWeights::rigid);
  CHECK(a.cylinder.band == 3.0f);
  // Unlike skinlab-cli's one model, the viewer always lists the cylinder: its --band stands beside any MODEL.
  CHECK(parse_viewer_args({"cat", "--band", "3"}).cylinder.band == 3.0f);
  CHECK(parse_viewer_args({"--weights", "own"}).view.weights == WeightSet{});
  a = parse_viewer_args({"cat", "--split-weights", "own,geodesic"});
  CHECK(a.view.split);
  CHECK(a.view.split_differs == SplitSetting::weights);
  CHECK((a.view.split_weights[0] == WeightSet{} && a.view.split_weights[1] == WeightSet{WeightMethod::geodesic}));
  CHECK(parse_viewer_args({"--split-methods", "dqs,cor"}).view.split_differs == SplitSetting::method);
  CHECK(message({"--weights", "paint"}).find("--weights") != std::string::npos);
  CHECK(message({"--split-weights", "own,smooth"}).find("--split-weights") != std::string::npos);
  CHECK(message({"--split-weights", "heat,heat"}).find("--split-weights") != std::string::npos);
  CHECK(message({"--split-methods", "lbs,dqs", "--split-weights", "own,heat"}).find("give one") != std::string::npos);
}

TEST_CASE("the lab mode shows the cylinder, or the MODEL given with --lab DIR (the cylinder listed after it)") {
  ViewerArgs a = parse_viewer_args({"--lab", "lab/student"});
  REQUIRE(a.models.size() == 1);
  CHECK(a.models[0].model == "cylinder");
  CHECK(a.view.lab);
  CHECK(a.view.split_differs == SplitSetting::lab);
  a = parse_viewer_args({"--lab", "lab/student", "cat", "--question", "Q24"});
  REQUIRE(a.models.size() == 1);  // make_slots lists the cylinder after it
  CHECK(a.models[0].model == "cat");
  CHECK(a.lab_question == "Q24");
  CHECK(message({"cat", "--question", "Q24"}).find("--question needs --lab DIR") != std::string::npos);
}
