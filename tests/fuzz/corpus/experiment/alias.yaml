kind: archetypes
title: &t x
caption: *t
