package org.smas.protocol;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;

/** Random valid messages of every type, with doubles from the whole finite range and the field's range. */
final class MessageArbitraries {
    private MessageArbitraries() {
    }

    static Arbitrary<Long> tags() {
        return Arbitraries.oneOf(Arbitraries.longs().between(0, 100_000), Arbitraries.longs().between(0, Long.MAX_VALUE));
    }

    static Arbitrary<Double> doubles() {
        return Arbitraries.oneOf(
                Arbitraries.doubles().between(-3, 3),
                Arbitraries.longs().map(Double::longBitsToDouble).filter(Double::isFinite),
                Arbitraries.of(0.0, -0.0, 1.0, Double.MIN_VALUE, Double.MAX_VALUE, 1.0E-5, 1.0E7, Math.PI));
    }

    static Arbitrary<Integer> robotIds() {
        return Arbitraries.integers().between(ObjectIds.WEST_FIRST, ObjectIds.EAST_LAST);
    }

    static Arbitrary<Integer> codes() {
        return Arbitraries.integers().between(0, 255);
    }

    static Arbitrary<String> tokens() {
        return Arbitraries.strings().withCharRange('!', '~').excludeChars(';').ofMinLength(1).ofMaxLength(20);
    }

    static Arbitrary<Integer> channels() {
        return Arbitraries.of(Channel.VISION, Channel.COACH, Channel.RCS);
    }

    static Arbitrary<VisionFrame> frames() {
        Arbitrary<List<SeenObject>> objects = Arbitraries.shuffle(5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)
                .flatMap(ids -> Arbitraries.integers().between(0, ids.size()).flatMap(n -> {
                    List<Arbitrary<SeenObject>> parts = new ArrayList<>();
                    for (int id : ids.subList(0, n)) {
                        parts.add(Combinators.combine(doubles(), doubles(), doubles())
                                .as((x, y, h) -> new SeenObject(id, ObjectIds.flagOf(id), x, y, h)));
                    }
                    return Combinators.combine(parts).as(list -> list);
                }));
        Arbitrary<Long> optionalLong = Arbitraries.oneOf(Arbitraries.just(-1L), Arbitraries.longs().between(0, Long.MAX_VALUE));
        Arbitrary<GameState> state = Arbitraries.of(GameState.class).injectNull(0.3);
        return Combinators.combine(tags(), Arbitraries.integers().between(0, 9999), Arbitraries.integers().between(0, 9999),
                        objects, optionalLong, optionalLong, state, Arbitraries.of(true, false))
                .as(VisionFrame::new);
    }

    static Arbitrary<CoachInstruction> instructions() {
        Arbitrary<TeamStrategy> team = Combinators.combine(codes(), codes()).as(TeamStrategy::new).injectNull(0.4);
        Arbitrary<List<PlayerInstruction>> players = Combinators.combine(robotIds(), codes(), codes())
                .as(PlayerInstruction::new).list().ofMaxSize(6);
        Arbitrary<List<SupportSpot>> spots = Combinators.combine(robotIds(), doubles(), doubles())
                .as(SupportSpot::new).list().ofMaxSize(3).uniqueElements(SupportSpot::robotId);
        return Combinators.combine(tags(), Arbitraries.oneOf(Arbitraries.just(-1L), tags()), team, players, spots)
                .as(CoachInstruction::new);
    }

    static Arbitrary<RobotAction> actions() {
        return Combinators.combine(tags(), robotIds(), doubles(), doubles(),
                        Arbitraries.of(ActionOp.MOVE, ActionOp.MOVE_AND_KICK),
                        Arbitraries.oneOf(Arbitraries.just(-1L), Arbitraries.longs().between(0, Long.MAX_VALUE)),
                        Arbitraries.oneOf(Arbitraries.just(0), robotIds()))
                .as(RobotAction::new);
    }

    static Arbitrary<CodedAction> codedActions() {
        return Combinators.combine(tags(), robotIds(), Arbitraries.integers().between(0, 2)).as(CodedAction::new);
    }

    static Arbitrary<PermitRequest> requests() {
        return Combinators.combine(tags(), Arbitraries.oneOf(Arbitraries.just(0), robotIds()),
                tokens().injectNull(0.3), tokens().injectNull(0.3)).as(PermitRequest::new);
    }

    static Arbitrary<Endpoint> endpoints() {
        return Combinators.combine(tokens(), Arbitraries.integers().between(1, 65535)).as(Endpoint::new);
    }

    static Arbitrary<PermitGrant> grants() {
        return Combinators.combine(tags(), robotIds(), Arbitraries.of(CoordinationMode.class), endpoints(), endpoints())
                .as((t, id, mode, vs, sim) -> new PermitGrant(t, id, ObjectIds.sideOf(id), mode, vs, sim));
    }

    static Arbitrary<PermitDecline> declines() {
        Arbitrary<String> text = tokens().list().ofMaxSize(5).map(words -> String.join(" ", words));
        return Combinators.combine(tags(), Arbitraries.integers().between(1, 255), text).as(PermitDecline::new);
    }

    static Arbitrary<VisionSubscription> subscriptions() {
        return Combinators.combine(channels(), tags(), Arbitraries.integers().between(1, 65535),
                Arbitraries.oneOf(Arbitraries.just(0), robotIds()), Arbitraries.of(true, false))
                .as(VisionSubscription::new);
    }

    static Arbitrary<Message> messages() {
        return Arbitraries.oneOf(frames(), instructions(), actions(), codedActions(), requests(), grants(), declines(),
                subscriptions(),
                Combinators.combine(channels(), tags()).as(Heartbeat::new),
                Combinators.combine(tags(), Arbitraries.of(GameState.class)).as(GameStateChange::new));
    }
}
