strokes: [[[
