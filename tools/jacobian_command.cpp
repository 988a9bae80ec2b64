// jointctl jacobian --robot FILE|NAME [--frame base|tool]: {"q": [...]} → {"jacobian": 6×n}
// (rows v then ω, at the tool point).
#include <ostream>

#include "kinematics/jacobian.hpp"
#include "tools/commands.hpp"
#include "tools/jsonl.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

int run_jacobian(cli::Args& args, std::istream& in, std::ostream& out, std::ostream&) {
  const kin::Model model = load_robot_option(args);
  const std::string frame = args.option("--frame").value_or("base");
  if (frame != "base" && frame != "tool")
    throw cli::UsageError("--frame: expected 'base' or 'tool', found '" + frame + "'");
  args.finish();
  const kin::ReferenceFrame ref = frame == "tool" ? kin::ReferenceFrame::kTool : kin::ReferenceFrame::kBase;
  kin::Data data(model);
  return run_jsonl(in, out, [&](const json::Value& line) {
    check_keys(line, {"q"});
    Jacobian J;
    kin::jacobian(model, data, get_joint_vector(line, "q", model.nq), J, ref);
    json::Value result = json::Value::object();
    result["jacobian"] = to_json(J);
    return result;
  });
}

}  // namespace jointd::tools
