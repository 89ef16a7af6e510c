# For the -P scripts whose checks must also see a refusal happen:
#   mpso_expect_failure(<what> <exit code> <output> <regex>)
# fails the script unless <what> exited non-zero with a message matching <regex>
# (failing for another reason is not the refusal under test).
function(mpso_expect_failure what rc out expect)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${what} was expected to fail with a message matching '${expect}', it succeeded")
  endif()
  if(NOT out MATCHES "${expect}")
    message(FATAL_ERROR "${what} failed, but no message matches '${expect}'")
  endif()
endfunction()
