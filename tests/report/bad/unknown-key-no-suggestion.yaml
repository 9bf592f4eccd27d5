# expect: 3:1: expected a key of an archetypes experiment, got unknown key 'colour' (known keys: kind, title, caption, author, size, dpi, style, tolerance, layout_accept, q_range, v_range, samples)
kind: archetypes
colour: red
