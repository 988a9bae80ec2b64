// jointctl fk --robot FILE|NAME [--all-frames]: {"q": [...]} → {"pose": 4×4 tool in base,
// "frames"?: [4×4 of frames 1..n]}.
#include <ostream>

#include "kinematics/forward_kinematics.hpp"
#include "tools/commands.hpp"
#include "tools/jsonl.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

int run_fk(cli::Args& args, std::istream& in, std::ostream& out, std::ostream&) {
  const kin::Model model = load_robot_option(args);
  const bool all_frames = args.flag("--all-frames");
  args.finish();
  kin::Data data(model);
  return run_jsonl(in, out, [&](const json::Value& line) {
    check_keys(line, {"q"});
    kin::forward_kinematics(model, data, get_joint_vector(line, "q", model.nq));
    json::Value result = json::Value::object();
    result["pose"] = to_json(data.oMtool.matrix());
    if (all_frames) {
      json::Value frames = json::Value::array();
      for (int i = 1; i <= model.nq; ++i)
        frames.push_back(to_json(data.oMi[static_cast<std::size_t>(i)].matrix()));
      result["frames"] = std::move(frames);
    }
    return result;
  });
}

}  // namespace jointd::tools
