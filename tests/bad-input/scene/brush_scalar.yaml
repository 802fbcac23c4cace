terrain: {source: dem.png}
brush: just_a_word
