// glimcook's bake options, one table (option_table.cpp): name, type, range, help
// text and the field each one sets. The parser, the validation of programmatic
// BakeOptions, `--help` (with each preset's default, resolved through the preset
// table) and the sweep's knobs are all generated from it. Commands that take bake
// options (bake, plan, sweep) share it; their own options (-o, --json, ...) are not
// in it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cooker/plan/bake_plan.h"
#include "platform/result.h"

namespace glim::cook {

struct BakeOptionSpec;

enum class OptionType : uint8_t {
  Int,      // an integer in [min, max]
  Number,   // a real number in [min, max] (or (min, max] with minExclusive)
  Choice,   // one of `choices` ("cube|hemisphere")
  Flag,     // no value
  Text,     // a path or free text
  List,     // repeatable NAME=VALUE (--effect)
};

struct BakeOptionSpec {
  std::string_view name;       // without the leading "--"
  OptionType type;
  std::string_view metavar;    // "N", "T", "auto|N"
  double min, max;             // Int / Number
  bool minExclusive;
  std::string_view choices;    // Choice; for Int a word that is also allowed ("auto")
  std::string_view help;       // what it does (defaults and range are appended by bakeOptionsHelp)
  // Sets the field from text; the error says what is allowed (without the option's name).
  Status (*set)(BakeOptions&, const std::string& value, const BakeOptionSpec& self);
  // The field's value as the user gave it, for validation; "" = unset (preset decides).
  std::string (*given)(const BakeOptions&);
  // What a bake with `settings` uses, for "default: draft X, default Y, high Z"; nullptr = no preset.
  std::string (*resolved)(const BakeSettings&);
};

const std::vector<BakeOptionSpec>& bakeOptionTable();
const BakeOptionSpec* findBakeOption(std::string_view name);  // "cube-res" or "--cube-res"

// The allowed values of a spec in words: "an integer in [1, 512]", "cube or hemisphere".
std::string allowedValues(const BakeOptionSpec& spec);

// Parses one option. `value` is ignored for flags. Errors name the option:
// "--cube-res must be an integer in [1, 512], got 0".
Status applyBakeOption(BakeOptions& options, const BakeOptionSpec& spec, const std::string& value);

// Every table option's range, on options set by a program; the first error names the option.
Status validateBakeOptions(const BakeOptions& options);

// The options' help, generated: one block per option with its text, its default per preset
// and its allowed values; `width` wraps the text.
std::string bakeOptionsHelp(int width = 100);

// Parses argv[first..] of a command: table options go to `options`, the rest (positionals
// and the command's own options) to `rest` in order, with the value after a command option
// named in `ownWithValue` kept next to it. Unknown "--x" options are errors.
Status parseBakeArgs(int argc, char** argv, int first, BakeOptions& options, std::vector<std::string>& rest,
                     const std::vector<std::string>& ownWithValue, const std::vector<std::string>& ownFlags);

}  // namespace glim::cook
