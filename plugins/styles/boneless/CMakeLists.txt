tsun_add_style(boneless boneless.cpp)
