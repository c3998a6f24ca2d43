#pragma once
// What the options shared by skinlab-cli and the viewer mean, read one way for
// both: numbers, --size WxH, a --show list, a joint by name or index, --skinning,
// --method, --fps, --blink, --script against the options it excludes, and the
// model options (MODEL's files one by one, the cylinder's weights). Each throws
// UsageError with a one-line message naming the option.
#include <climits>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "app/common/options.hpp"
#include "core/io/model_loader.hpp"
#include "gpu/display_options.hpp"

namespace skinlab {

// The model when the command line names none: the project's own cat (assets/cat).
const char* default_model_name();

// `text` as a finite number (std::from_chars, the whole of it).
double parse_number(const std::string& option, const std::string& text);
// `text` as a whole number, at least `min_value`.
int parse_integer(const std::string& option, const std::string& text, int min_value = INT_MIN);

// --size WIDTHxHEIGHT, each from 16 to 8192.
glm::ivec2 parse_size(const std::string& text);

// A --show list: comma-separated items, each handed to `item`, which turns it on
// and returns false for one it does not know; that one is refused, the message
// listing `known` ("mesh, skeleton, ..."). Empty items are skipped.
void for_each_show_item(const std::string& list, const char* known, const std::function<bool(std::string_view)>& item);

// The one reading of a --show list, skinlab-cli render's and the viewer's: every
// item off (colouring shaded) but the texture, then each named item on. A textured
// model's mesh is drawn textured unless the list says `untextured`; `texture` is
// taken and changes nothing. Items beyond these go to `extra` (the viewer's panel
// and split); `known` lists every item for the message refusing another.
inline constexpr const char* kCommonShowItems =
    "mesh, skeleton, weights, ground, bind, wireframe, axes, texture, untextured";
void read_show_list(const std::string& list, const std::string& known, gpu::DisplayOptions& d,
                    const std::function<bool(std::string_view)>& extra = {});

// --clip NAME: the index of that clip of `model`, refused as "--clip: MODEL has no
// clip 'NAME' (it has A, B, C)" (or "MODEL has no clips").
int require_clip(const Model& model, const std::string& name);

// A joint of `model` by name or index: an exact name first, else an index below
// the joint count; -1 when neither.
int find_joint(const Model& model, const std::string& text);
// The same, refused as "OPTION: MODEL has no joint 'TEXT' (a name, or an index from 0 to N-1)".
int require_joint(const Model& model, const std::string& option, const std::string& text);

// --skinning gpu|cpu.
gpu::Skinning parse_skinning(const std::string& text);
// --method lbs|dqs (core/skin/skinning_method.hpp's names).
SkinningMethod parse_method(const std::string& text);
// --cor-sigma S: the centres of rotation's sigma, a number > 0 (as a float: Error
// for one that rounds to 0 or overflows).
float parse_cor_sigma(const std::string& text);
// --fps N: a frame rate in (0, 1000].
double parse_fps(const std::string& text);
// --blink AMOUNT: how far the eyelids are shut, 0 (open) to 1 (closed).
float parse_blink(const std::string& text);
// --script chooses the pose: refused with --frame, --clip or --bind.
void refuse_with_script(const Options& options);

// MODEL's files one by one, in the order docs/formats.md names them.
inline constexpr const char* kFileOptions[] = {"--mesh", "--skeleton", "--animation", "--texture", "--names"};
bool is_file_option(std::string_view name);
// The request's field for one of kFileOptions.
std::string& file_field(ModelRequest& request, std::string_view option);
// Every option that says what the model is (the file options, --weights and
// --band) followed by `options`, for a command's list.
std::vector<OptionUse> with_model_options(std::vector<OptionUse> options);
// What MODEL may be, for the help of the programs that take one.
std::string model_argument_meaning();

}  // namespace skinlab
