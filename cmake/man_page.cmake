# Writes motorka.1 from the commands' own --help (cmake -P, run after motorka is built):
#   -DMOTORKA=<binary> -DHELP2MAN=<help2man> -DOUT=<motorka.1> -DWORK=<folder for the include file>
# help2man makes the page from `motorka --help` and `--version`; each subcommand's --help is
# included as a section of its own, so every option a command takes is on the page.
set(include_file ${WORK}/motorka.h2m)
set(sections "[DESCRIPTION]\nmotorka draws the scenes of a graphics course's incremental rendering engine with Vulkan, headless (render, bench) or in a window (demo), measures what accuracy costs against an exact CPU reference, and tests frames against golden images (compare, check).\n")
foreach(command render demo bench compare check)
  execute_process(COMMAND ${MOTORKA} ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "motorka ${command} --help failed (${status})")
  endif()
  # roff: a backslash is \e, a hyphen \-, and a line may not begin with a dot or an apostrophe.
  string(REPLACE "\\" "\\e" help "${help}")
  string(REPLACE "-" "\\-" help "${help}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
  string(TOUPPER ${command} title)
  string(APPEND sections "[COMMAND: ${title}]\n.nf\n${help}.fi\n")
endforeach()
string(APPEND sections "[SEE ALSO]\nThe README and docs/ of the motorka sources: docs/scenes.md (scene files), docs/ground\\-truth.md (the reference), docs/check.md (frame tests), docs/architecture.md (the code).\n")
file(WRITE ${include_file} "${sections}")
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
                        "--name=a small, exact Vulkan 3D engine" --include=${include_file} --output=${OUT} ${MOTORKA}
                RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed: ${errors}")
endif()
