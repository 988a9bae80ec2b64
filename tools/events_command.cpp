// jointctl events: the daemon's events (jointd/events, transient local: the last 100 first).
#include <iostream>
#include <thread>

#include "tools/commands.hpp"
#include "tools/dds_json.hpp"

namespace jointd::tools {

int run_events(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  const bool follow = args.flag("--follow");
  args.finish();

  int status = 0;
  const std::unique_ptr<DdsClient> c = connect(o, false, "events", out, err, status);
  if (!c) return status;
  DdsClient& client = *c;
  if (!client.wait_info(o.deadline())) {
    err << "jointctl events: " << o.no_answer() << client.silence_hint() << '\n';
    return 2;
  }
  const auto deadline = o.deadline();
  while (!client.events_matched() && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  // Without --follow: the history, i.e. what arrives until the line stays quiet for a moment.
  constexpr auto kQuiet = std::chrono::milliseconds(300);
  jointd_msgs::Event e;
  for (;;) {
    const auto until = follow ? Clock::time_point::max() : Clock::now() + kQuiet;
    if (!client.next_event(e, until)) break;
    out << json::dump(event_json(e)) << '\n' << std::flush;
  }
  return 0;
}

}  // namespace jointd::tools
