#pragma once

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace swarmtrack::cli {

// Exit codes shared by every subcommand.
constexpr int kExitSuccess = 0;
constexpr int kExitFailure = 1;  // the work itself failed (I/O, cancelled)
constexpr int kExitUsage = 2;    // invalid options or input

// A small option parser that binds "--name value" options to variables,
// typically the fields of an options struct, so defaults show in --help.
//
//   ArgParser args("simulate", "Generate a simulated swarm.");
//   args.Add("--objects", &options.num_objects, "N", "number of objects");
//   args.Required("--out", &out_dir, "DIR", "output folder");
//   if (auto exit_code = args.Parse(argc, argv, std::cout, std::cerr)) return *exit_code;
class ArgParser {
 public:
  ArgParser(std::string command, std::string summary);

  void Add(const std::string& name, std::string* value, const std::string& value_name,
           const std::string& help);
  void Add(const std::string& name, double* value, const std::string& value_name,
           const std::string& help);
  void Add(const std::string& name, int* value, const std::string& value_name,
           const std::string& help);
  void Add(const std::string& name, int64_t* value, const std::string& value_name,
           const std::string& help);
  void Add(const std::string& name, std::optional<std::string>* value,
           const std::string& value_name, const std::string& help);
  // A value restricted to a fixed set of words.
  void AddChoice(const std::string& name, std::string* value, std::vector<std::string> choices,
                 const std::string& help);
  // A switch without value: present means true.
  void AddFlag(const std::string& name, bool* value, const std::string& help);
  // A value set through `set`, which returns an error or "" (e.g. a field of
  // an options table); `default_text` shows in --help and puts it back.
  void AddCustom(const std::string& name, const std::string& value_name, const std::string& help,
                 const std::string& default_text, std::function<std::string(const std::string&)> set);
  // A switch without value that runs `on` when present.
  void AddSwitch(const std::string& name, const std::string& help, std::function<void()> on);
  // Like Add(string) but must be given.
  void Required(const std::string& name, std::string* value, const std::string& value_name,
                const std::string& help);
  // Free text printed after the option list.
  void SetEpilog(std::string text) { epilog_ = std::move(text); }

  // Parses argv[1..] (argv[0] is the subcommand name). Returns nullopt to go
  // on, or an exit code: 0 after --help, kExitUsage after an error (printed).
  std::optional<int> Parse(int argc, char** argv, std::ostream& out, std::ostream& err);

  // True when the option appeared on the command line.
  bool Given(const std::string& name) const;
  // Names the given options behind each of `problems` (from `validate`,
  // which re-checks the bound variables): an option is named when putting
  // it back to its default makes the problem go away; `validate` runs once
  // more at the end with every variable as given. Returns
  // "--option: problem", or the problem alone when no single option explains it.
  std::vector<std::string> NameOptions(const std::vector<std::string>& problems,
                                       const std::function<std::vector<std::string>()>& validate);
  void PrintUsage(std::ostream& out) const;

 private:
  struct Option {
    std::string name;
    std::string value_name;  // empty for flags
    std::string help;
    std::string default_text;
    bool required = false;
    bool given = false;
    std::function<std::string(const std::string&)> set;  // returns an error or ""
  };
  void AddOption(Option option);

  std::string command_;
  std::string summary_;
  std::string epilog_;
  std::vector<Option> options_;
  std::map<std::string, std::string> given_values_;  // option name -> value as given
};

}  // namespace swarmtrack::cli
