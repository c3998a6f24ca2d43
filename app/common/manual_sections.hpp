#pragma once
// The sections that the manual pages of skinlab-cli and the viewer share: the
// environment variables they read, and the files they read beside themselves
// (core/io/program_files.hpp's layout).
#include <initializer_list>
#include <string_view>

#include "app/common/man_page.hpp"

namespace skinlab {

// ENVIRONMENT: the variables named (of SKINLAB_FONT, SKINLAB_TP_CAT, SKINLAB_IMPORTER,
// SKINLAB_IMPORT_MEMORY_MB, SKINLAB_IMPORT_CPU_SECONDS, SKINLAB_TRACE_START), each
// with what it changes.
void describe_environment(ManPage& page, std::initializer_list<std::string_view> names);

// FILES: the project's cat and the importer's helper, where the program finds them.
void describe_files(ManPage& page);

}  // namespace skinlab
