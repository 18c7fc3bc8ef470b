# kneering_warnings(target): the project's warning set, for our own code only.
function(kneering_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  # The solver's 32- and 64-byte lanes (core/src/rod/lanes.hpp) never cross a call
  # between differently compiled code: the compilers' note on their ABI is moot.
  target_compile_options(${target} PRIVATE -Wno-psabi)
endfunction()

# kneering_sanitize(target): ASan + UBSan when KNEERING_SANITIZE is on.
function(kneering_sanitize target)
  if(KNEERING_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
