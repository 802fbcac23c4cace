tsun_add_style(outline outline.cpp)
