"""One pull of a tool: its metrics, bed lift, analytical drafts and picture; imports lab and io."""
