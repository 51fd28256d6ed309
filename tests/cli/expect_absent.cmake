# cmake -DABSENT=path [-DABSENT2=path] -P expect_absent.cmake: fails if either path exists (a failed command
# must leave no output, not even a partial one).
foreach(p ${ABSENT} ${ABSENT2})
  if(EXISTS ${p})
    message(FATAL_ERROR "${p} exists after a failed run")
  endif()
endforeach()
