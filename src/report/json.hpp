#pragma once
// (to be written: a small JSON value and writer, 17 significant digits, null for non-finite)
