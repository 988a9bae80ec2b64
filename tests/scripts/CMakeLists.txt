# The demo's CAN-trace table (scripts/can_frames_by_kind.py) on a trace jointd really wrote.
add_test(NAME demo_frames_by_kind
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/can_frames_by_kind_test.sh ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR})
set_tests_properties(demo_frames_by_kind PROPERTIES SKIP_RETURN_CODE 77)

# scripts/book-moves.sh, the book's semicircle (trapezoid vs jerk-limited) and the cube diagonal.
add_test(NAME book_moves_script
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/book_moves_test.sh ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR})
set_tests_properties(book_moves_script PROPERTIES TIMEOUT 300)
