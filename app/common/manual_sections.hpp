#pragma once
// The sections that the manual pages of skinlab-cli and the viewer share: the
// environment variables they read, and the files they read beside themselves
// (core/io/program_files.hpp's layout).
#include <initializer_list>
#include <string_view>

#include "app/common/man_page.hpp"

namespace skinlab {

// A page's last sections: ENVIRONMENT, the variables named (of SKINLAB_FONT,
// SKINLAB_TP_CAT, SKINLAB_IMPORTER, SKINLAB_IMPORT_MEMORY_MB, SKINLAB_IMPORT_CPU_SECONDS,
// SKINLAB_TRACE_START, SKINLAB_LAB_PROJECT, SKINLAB_LAB_BUILD_ROOT,
// SKINLAB_LAB_CPU_SECONDS) with what each changes; EXIT STATUS; FILES, the project's
// cat and the importer's helper where the program finds them, and with `lab_files`
// the lab's project and its build folders (skinlab-cli grade); SEE ALSO.
void closing_sections(ManPage& page, std::initializer_list<std::string_view> variables, std::string_view exit_status,
                      std::string_view see_also, bool lab_files = false);

}  // namespace skinlab
