add_subdirectory(plan_demo)
