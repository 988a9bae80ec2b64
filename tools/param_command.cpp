// jointctl param list | get NAME | set NAME VALUE | save FILE: a running jointd's live
// parameters (docs/params.md). list and get read jointd/params; set sends command kind 8
// (set_param: the robot file's key path and the value as written in the file) and prints its
// ack; save writes the robot file jointd started with, changed to the values now, through
// config/yaml_edit (comments and layout kept), and reads it back to prove it.
// Exit status: 0 ok, 1 refused (set) / unknown name (get) / file not written (save), 2 usage
// error or no answer.
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/suggest.hpp"
#include "config/diagnostics.hpp"
#include "config/yaml_edit.hpp"
#include "controller_config/controller_config.hpp"
#include "controller_config/param_table.hpp"
#include "protocol/command.hpp"
#include "protocol/dds/convert.hpp"
#include "tools/commands.hpp"
#include "tools/dds_json.hpp"

namespace jointd::tools {

namespace {

json::Value entry_json(const protocol::ParamEntry& e) {
  json::Value v = json::Value::object();
  v["name"] = e.name;
  v["value"] = e.value;
  v["unit"] = e.unit;
  v["at_rest_only"] = e.at_rest_only;
  return v;
}

std::optional<protocol::ParamList> fetch(DdsClient& client, const DdsCommandOptions& o,
                                         std::string_view verb, std::ostream& err) {
  jointd_msgs::ParamList m;
  if (!client.next_params(m, o.deadline())) {
    err << "jointctl param " << verb << ": " << o.no_answer() << " (no jointd/params)"
        << client.silence_hint() << '\n';
    return std::nullopt;
  }
  return dds::from_msg(m);
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

int save(const DdsCommandOptions& o, const std::string& output, std::optional<std::string> from,
         std::ostream& out, std::ostream& err) {
  int status = 0;
  const std::unique_ptr<DdsClient> client = connect(o, false, "param save", out, err, status);
  if (!client) return status;
  const std::optional<protocol::ParamList> live = fetch(*client, o, "save", err);
  if (!live) return 2;
  const std::string original = from ? *from : live->file;
  std::ifstream in(original, std::ios::binary);
  if (!in) {
    err << "jointctl param save: cannot read " << original
        << " (the file jointd started with; name another with --from FILE)\n";
    return 1;
  }
  std::stringstream whole;
  whole << in.rdbuf();
  std::string text = whole.str();
  std::map<std::string, double> now;
  for (const protocol::ParamEntry& e : live->entries) now[e.name] = e.value;

  // Each round writes FILE, reads it back with jointd's loader and edits what still reads
  // otherwise than the running values — a key the file lacked may be derived from one just
  // written (min_following_error from following_error) — until FILE reads as jointd runs.
  std::size_t changed = 0;
  const auto write = [&] {
    std::ofstream f(output, std::ios::binary);
    f << text;
    if (!f) err << "jointctl param save: cannot write " << output << '\n';
    return static_cast<bool>(f);
  };
  for (int round = 0;; ++round) {
    if (round > 0 && !write()) return 1;
    daemon::ControllerConfig c;
    try {
      c = daemon::load_controller_config(round == 0 ? original : output);
    } catch (const std::exception& e) {
      err << "jointctl param save: " << (round == 0 ? original : output)
          << " does not load: " << e.what() << '\n';
      return 1;
    }
    const daemon::Tunables in_file = daemon::tunables_of(c);
    const std::vector<daemon::ParamSpec> table = daemon::param_table(c);
    std::map<std::string, config::YamlEdit> edits;  // per file key
    for (const daemon::ParamSpec& p : table) {
      const auto it = now.find(p.name);
      if (it == now.end()) {
        err << "jointctl param save: " << p.name << " is in " << original
            << " but not among jointd's parameters: is this the file it runs?\n";
        return 1;
      }
      const double was = daemon::value(in_file, p);
      if (std::abs(was - it->second) <= 1e-12 * std::max(1.0, std::abs(it->second))) continue;
      if (round == 0) {
        ++changed;
        json::Value line = json::Value::object();
        line["name"] = p.name;
        line["from"] = was;
        line["to"] = it->second;
        out << json::dump(line) << '\n';
      }
      if (!p.file_per_joint) {
        edits[p.name] = {p.file_path, format(it->second)};
        continue;
      }
      // One value per joint, written whole: a single number when they are all equal.
      std::vector<double> v;
      for (const daemon::ParamSpec& q : table)
        if (q.kind == p.kind) v.push_back(now[q.name]);
      bool same = true;
      for (double x : v) same = same && x == v.front();
      std::string text_value = same ? format(v.front()) : "[";
      for (std::size_t j = 0; !same && j < v.size(); ++j)
        text_value += (j ? ", " : "") + format(v[j]) + (j + 1 == v.size() ? "]" : "");
      edits[p.file_path[0] + "." + p.file_path[1]] = {p.file_path, text_value};
    }
    if (edits.empty()) {
      if (round == 0 && !write()) return 1;  // nothing changed: FILE is the file's copy
      break;
    }
    if (round == 3) {
      err << "jointctl param save: " << output << " still reads " << edits.begin()->first
          << " otherwise than jointd runs it\n";
      return 1;
    }
    try {
      for (const auto& [name, e] : edits) text = config::apply_yaml_edit(text, e);
    } catch (const std::exception& e) {
      err << "jointctl param save: " << original << ": " << e.what() << '\n';
      return 1;
    }
  }
  json::Value summary = json::Value::object();
  summary["saved"] = output;
  summary["from"] = original;
  summary["changed"] = changed;
  out << json::dump(summary) << '\n';
  return 0;
}

}  // namespace

int run_param(cli::Args& a, std::istream&, std::ostream& out, std::ostream& err) {
  const DdsCommandOptions o = read_dds_options(a);
  const std::optional<std::string> from = a.option("--from");
  const std::optional<std::string> verb = a.positional(0);
  if (!verb) throw cli::UsageError("param: expected list, get NAME, set NAME VALUE or save FILE");
  const std::optional<std::string> first = a.positional(1);
  const std::optional<std::string> second = a.positional(2);
  a.finish();
  const std::vector<std::string> verbs{"list", "get", "set", "save"};
  if (*verb == "save") {
    if (!first) throw cli::UsageError("param save: expected the output FILE");
    return save(o, *first, from, out, err);
  }
  if (from) throw cli::UsageError("param " + *verb + ": --from is for save only");
  if (*verb == "list" || *verb == "get") {
    if (*verb == "get" && !first) throw cli::UsageError("param get: expected a parameter NAME");
    if (*verb == "list" && first) throw cli::UsageError("param list takes no NAME: " + *first);
    int status = 0;
    const std::unique_ptr<DdsClient> client = connect(o, false, "param " + *verb, out, err, status);
    if (!client) return status;
    const std::optional<protocol::ParamList> list = fetch(*client, o, *verb, err);
    if (!list) return 2;
    std::vector<std::string> names;
    for (const protocol::ParamEntry& e : list->entries) {
      if (*verb == "list") out << json::dump(entry_json(e)) << '\n';
      if (*verb == "get" && e.name == *first) {
        out << json::dump(entry_json(e)) << '\n';
        return 0;
      }
      names.push_back(e.name);
    }
    if (*verb == "list") return 0;
    const std::string why = "unknown parameter '" + *first + "'" + cli::did_you_mean(*first, names) +
                            " (jointctl param list names them)";
    json::Value v = json::Value::object();
    v["name"] = *first;
    v["error"] = why;
    out << json::dump(v) << '\n';
    err << "jointctl param get: " << why << '\n';
    return 1;
  }
  if (*verb == "set") {
    if (!first || !second) throw cli::UsageError("param set: expected NAME VALUE");
    int status = 0;
    const std::unique_ptr<DdsClient> client = connect(o, true, "param set", out, err, status);
    if (!client) return status;
    if (!client->wait_ready_for_commands(o.deadline())) {
      err << "jointctl param set: " << o.no_answer() << client->silence_hint() << '\n';
      return 2;
    }
    jointd_msgs::Command m;
    m.id(fresh_command_id());
    m.kind(static_cast<std::uint8_t>(protocol::CommandKind::kSetParams));
    m.speed_scale(1.0);
    m.param_name(*first);
    m.param_value(*second);
    client->send(m);
    const std::optional<jointd_msgs::CommandAck> ack = client->wait_ack(m.id(), o.deadline());
    if (!ack) {
      err << "jointctl param set: jointd on DDS domain " << o.participant.domain_id
          << " did not answer set_param (command " << m.id() << ") within " << o.timeout_s
          << " s\n";
      return 2;
    }
    out << json::dump(ack_json(*ack)) << '\n' << std::flush;
    if (!ack->accepted()) err << "jointctl param set: " << ack->reason() << '\n';
    return ack->accepted() ? 0 : 1;
  }
  throw cli::UsageError("unknown verb '" + *verb + "'" + cli::did_you_mean(*verb, verbs) +
                   " (list, get, set, save)");
}

}  // namespace jointd::tools
