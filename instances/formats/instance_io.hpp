// Reading and writing instances in every supported format, chosen by flag, content or name.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "instances/base/enum_names.hpp"
#include "instances/instance.hpp"

namespace osvp {

enum class InstanceFormat { kNative, kOrlibRows, kOrlibRail, kSteiner, kMatrixMarket, kMps, kLp };

inline constexpr EnumNames<InstanceFormat, 7> kInstanceFormatNames{{
    {InstanceFormat::kNative, "native"},
    {InstanceFormat::kOrlibRows, "orlib"},
    {InstanceFormat::kOrlibRail, "rail"},
    {InstanceFormat::kSteiner, "steiner"},
    {InstanceFormat::kMatrixMarket, "mtx"},
    {InstanceFormat::kMps, "mps"},
    {InstanceFormat::kLp, "lp"},
}};

// Names accepted by --format: native, orlib, rail, steiner, mtx, mps, lp.
std::optional<InstanceFormat> instance_format_from_name(const std::string& name);
std::string instance_format_name(InstanceFormat format);
std::vector<std::string> instance_format_names();

// Input: the native magic line or "%%MatrixMarket" by content; otherwise by name: data.N or
// stn* -> steiner, rail* -> rail, anything else -> OR-Library rows.
// `content` is the file's bytes (its start is enough); the first form reads the file.
InstanceFormat detect_input_format(const std::string& path, std::string_view content);
InstanceFormat detect_input_format(const std::string& path);
// Output by extension: .osvp, .txt (OR-Library rows), .mps, .lp, .mtx.
InstanceFormat detect_output_format(const std::string& path);

Instance read_instance(const std::string& path,
                       std::optional<InstanceFormat> format = std::nullopt);
// Atomic: the destination is complete or untouched.
void write_instance(const Instance& instance, const std::string& path,
                    std::optional<InstanceFormat> format = std::nullopt);

}  // namespace osvp
