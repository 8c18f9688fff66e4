# Checks that every relative link of some Markdown files resolves to a file or folder inside the
# repository, so that the README and docs/ never point at something that is not there.
#   cmake -DROOT=<repository> -DFILES=README.md,docs/model.md -P check_markdown_links.cmake
# FILES: comma-separated, relative to ROOT. Checked: inline links and images [text](target), reference
# definitions [id]: target, and HTML src="..." / href="...". Not checked: URLs with a scheme
# (https:, mailto:, ...), protocol-relative //host links and pure anchors (#section); an anchor
# or query after a path is dropped and only the path is checked. Text in fenced code blocks and in
# inline code spans is not Markdown and is skipped. A leading "/" and a path that leaves ROOT are
# errors: a reader of the repository cannot follow them.
# Prints every broken link as FILE:LINE: message and fails when there is one.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED ROOT OR NOT DEFINED FILES)
  message(FATAL_ERROR "usage: cmake -DROOT=<dir> -DFILES=<a.md,b.md> -P check_markdown_links.cmake")
endif()
string(REPLACE "," ";" FILES "${FILES}")
get_filename_component(root "${ROOT}" ABSOLUTE)

set(broken 0)
set(checked 0)

# Checks one link target written in `file` (absolute) at `lineNumber`.
function(check_target file lineNumber target)
  string(STRIP "${target}" target)
  # <path with spaces> and [text](path "title"): the path alone.
  if(target MATCHES "^<([^>]*)>")
    set(target "${CMAKE_MATCH_1}")
  else()
    string(REGEX REPLACE "[ \t].*$" "" target "${target}")
  endif()
  if(target STREQUAL "" OR target MATCHES "^#" OR target MATCHES "^[A-Za-z][A-Za-z0-9+.-]*:" OR target MATCHES "^//")
    return() # an anchor, a URL or nothing
  endif()
  string(REGEX REPLACE "[?#].*$" "" path "${target}")
  string(REPLACE "%20" " " path "${path}")
  file(RELATIVE_PATH shown "${root}" "${file}")
  math(EXPR count "${checked} + 1")
  set(checked ${count} PARENT_SCOPE)
  if(path MATCHES "^/")
    message("${shown}:${lineNumber}: '${target}' is an absolute path; write a link relative to the file")
    math(EXPR count "${broken} + 1")
    set(broken ${count} PARENT_SCOPE)
    return()
  endif()
  get_filename_component(dir "${file}" DIRECTORY)
  get_filename_component(resolved "${dir}/${path}" ABSOLUTE)
  string(LENGTH "${root}/" rootLength)
  string(SUBSTRING "${resolved}/" 0 ${rootLength} prefix)
  if(NOT prefix STREQUAL "${root}/")
    message("${shown}:${lineNumber}: '${target}' points outside the repository")
    math(EXPR count "${broken} + 1")
    set(broken ${count} PARENT_SCOPE)
  elseif(NOT EXISTS "${resolved}")
    message("${shown}:${lineNumber}: '${target}' does not exist")
    math(EXPR count "${broken} + 1")
    set(broken ${count} PARENT_SCOPE)
  endif()
endfunction()

foreach(relative IN LISTS FILES)
  if(relative STREQUAL "")
    continue()
  endif()
  set(file "${root}/${relative}")
  if(NOT EXISTS "${file}")
    message("${relative}: the file to check does not exist")
    math(EXPR broken "${broken} + 1")
    continue()
  endif()
  file(READ "${file}" text)
  # One list element per line. ';' separates list elements and '[' ']' make CMake keep a ';' inside
  # them, so all three are masked first and restored per line.
  string(REPLACE ";" "@MSTS_SEMICOLON@" text "${text}")
  string(REPLACE "[" "@MSTS_OPEN@" text "${text}")
  string(REPLACE "]" "@MSTS_CLOSE@" text "${text}")
  string(REPLACE "\r" "" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(lineNumber 0)
  set(fence "")
  foreach(line IN LISTS lines)
    math(EXPR lineNumber "${lineNumber} + 1")
    string(REPLACE "@MSTS_SEMICOLON@" ";" line "${line}")
    string(REPLACE "@MSTS_OPEN@" "[" line "${line}")
    string(REPLACE "@MSTS_CLOSE@" "]" line "${line}")
    if(line MATCHES "^[ ]*(```|~~~)")
      if(fence STREQUAL "")
        set(fence "${CMAKE_MATCH_1}")
      elseif(fence STREQUAL CMAKE_MATCH_1)
        set(fence "")
      endif()
      continue()
    endif()
    if(NOT fence STREQUAL "")
      continue()
    endif()
    string(REGEX REPLACE "``[^`]*``" "" line "${line}")
    string(REGEX REPLACE "`[^`]*`" "" line "${line}")
    # Reference definitions: [id]: target
    if(line MATCHES "^ ? ? ?\\[[^]]+\\]:[ \t]+(.+)$")
      check_target("${file}" ${lineNumber} "${CMAKE_MATCH_1}")
      continue()
    endif()
    # Inline links and images: ](target). One match at a time: a list of matches would hold
    # brackets again.
    set(rest "${line}")
    while(rest MATCHES "\\]\\(([^)]*)\\)(.*)$")
      set(rest "${CMAKE_MATCH_2}")
      check_target("${file}" ${lineNumber} "${CMAKE_MATCH_1}")
    endwhile()
    # HTML: src="..." and href="..."
    set(rest "${line}")
    while(rest MATCHES "(src|href)=\"([^\"]*)\"(.*)$")
      set(rest "${CMAKE_MATCH_3}")
      check_target("${file}" ${lineNumber} "${CMAKE_MATCH_2}")
    endwhile()
  endforeach()
endforeach()

if(broken GREATER 0)
  message(FATAL_ERROR "${broken} broken link(s) (of ${checked} relative links checked)")
endif()
message("all ${checked} relative links resolve")
