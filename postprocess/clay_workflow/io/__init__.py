"""Reading what the decks write and running liggghts-clay; imports no other room."""
