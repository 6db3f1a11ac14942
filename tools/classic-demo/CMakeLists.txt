# tumble-classic-demo: what `make run` starts until the launcher exists. Headless: drops every Ball and Spring
# Toy body and plays a pool break with the classic library, and prints a short summary.
add_executable(tumble-classic-demo main.cpp)
target_link_libraries(tumble-classic-demo PRIVATE Tumble::classic tumble_strict_warnings)
