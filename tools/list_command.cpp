// jointctl list: the controllers answering on the DDS domain (their participants' presence,
// protocol/dds/presence.hpp), one JSON object each.
#include <iostream>

#include "tools/commands.hpp"
#include "tools/dds_json.hpp"
#include "tools/json.hpp"

namespace jointd::tools {

int run_list(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  const DdsCommandOptions o = read_dds_options(args);
  args.finish();
  if (o.controller) throw cli::UsageError("list takes no --controller: it lists them all");
  DdsClient client(o.participant, DdsClient::Deferred{});
  const std::vector<dds::ControllerPresence> found =
      client.wait_controllers(o.deadline(), kControllerWindow);
  if (found.empty()) {
    err << "jointctl list: " << o.no_answer() << '\n';
    return 2;
  }
  for (const dds::ControllerPresence& c : found) {
    json::Value v = json::Value::object();
    v["name"] = c.name;
    v["robot"] = c.robot;
    v["host"] = c.host;
    v["pid"] = c.pid;
    v["security"] = c.secured ? "secured" : "unsecured";
    out << json::dump(v) << '\n';
  }
  return 0;
}

}  // namespace jointd::tools
