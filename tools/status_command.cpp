// jointctl status: the daemon's status snapshots (jointd/status) as JSON Lines.
#include <iostream>

#include "tools/commands.hpp"
#include "tools/dds_json.hpp"

namespace jointd::tools {

int run_status(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  const bool watch = args.flag("--watch");
  const double count = args.number_option("--count", watch ? 0 : 1);
  if (count < 0 || count != static_cast<double>(static_cast<long long>(count)))
    throw cli::UsageError("--count: expected a whole number >= 0 (0 with --watch: until stopped)");
  if (!watch && count == 0) throw cli::UsageError("--count 0 needs --watch");
  args.finish();

  int status = 0;
  const std::unique_ptr<DdsClient> c = connect(o, false, "status", out, err, status);
  if (!c) return status;
  DdsClient& client = *c;
  const std::optional<protocol::ControllerInfo> info = client.wait_info(o.deadline());
  if (!info) {
    err << "jointctl status: " << o.no_answer() << client.silence_hint() << '\n';
    return 2;
  }
  jointd_msgs::Status s;
  for (long long n = 0; count == 0 || n < static_cast<long long>(count); ++n) {
    if (!client.next_status(s, o.deadline())) {
      err << "jointctl status: no status sample within " << o.timeout_s << " s (after " << n
          << ")\n";
      return n == 0 ? 2 : 1;
    }
    out << json::dump(status_json(s, *info)) << '\n' << std::flush;
  }
  return 0;
}

}  // namespace jointd::tools
