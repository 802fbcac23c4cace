tsun_add_style(raindrop raindrop.cpp)
