tsun_add_style(hemp_fiber hemp_fiber.cpp)
